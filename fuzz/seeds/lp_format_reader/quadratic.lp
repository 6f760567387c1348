\ Quadratic terms in the objective and in a constraint (both rejected).
Minimize
 obj: x + y + [ x ^ 2 + 4 x * y + 2 y ^ 2 ] / 2
Subject To
 c1: x + y >= 1
 q1: x + [ x * y ] <= 4
 q2: x^2 + y <= 3
End
