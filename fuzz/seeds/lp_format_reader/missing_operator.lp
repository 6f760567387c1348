\ Terms without an operator between them, text after a right-hand side (all rejected).
Minimize
 obj: x y
Subject To
 c: x1 x2 <= 10
 d: 2 3 x >= 1
 e: x <= 10 y
 f: x + y <= 1 g: x >= 0
End
