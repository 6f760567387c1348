\* expect-error: quadratic_objective\.lp:4:18: field 'objective': quadratic objectives are not supported \(found '\^'\)
\ malformed: a squared term in the objective
Maximize
 obj: 3 x1 + 2 x1^2
Subject To
 cap: x1 + x2 <= 10
End
