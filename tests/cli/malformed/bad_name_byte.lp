\* expect-error: bad_name_byte\.lp:4:16: field 'objective': 'x2\\xff' is not a name: character '\\xff'
\ malformed: a byte no name may hold (escaped in the message)
Maximize
 obj: 3 x1 + x2ÿ
Subject To
 cap: x1 + x2 <= 10
End
