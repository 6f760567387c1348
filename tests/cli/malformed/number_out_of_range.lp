\* expect-error: number_out_of_range\.lp:6:18: field 'Subject To': bad number '1e400' \(out of the range of double\)
\ malformed: a right-hand side beyond the range of double
Maximize
 obj: 3 x1 + 2 x2
Subject To
 cap: x1 + x2 <= 1e400
End
