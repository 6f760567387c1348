Minimize
 obj: x + y
Subject To
 c: x + y = 1e40
End
