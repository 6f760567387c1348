Minimize
 obj: x
Subject To
 c: x1 x2 <= 10
End
