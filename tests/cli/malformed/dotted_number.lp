\* expect-error: dotted_number\.lp:4:7: field 'objective': bad number '3\.0\.1'
\ malformed: a coefficient that is a number only up to its second period
Maximize
 obj: 3.0.1 x1 + 2 x2
Subject To
 cap: x1 + x2 <= 10
End
