\* expect-error: missing_operator\.lp:6:10: field 'constraint 'cap'': two terms without an operator: 'x2' follows 'x1'
\ malformed: two terms without an operator (not x1 + x2)
Maximize
 obj: 3 x1 + 2 x2
Subject To
 cap: x1 x2 <= 10
End
