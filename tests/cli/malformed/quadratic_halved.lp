\* expect-error: quadratic_halved\.lp:4:19: field 'objective': quadratic objectives are not supported \(found '\['\)
\ malformed: the quadratic objective syntax [ ... ] / 2
Maximize
 obj: 3 x1 + x2 + [ x1 ^ 2 ] / 2
Subject To
 cap: x1 + x2 <= 10
End
