Minimize
 obj: x + y
Subject To
 c: x + y <= 1e40
 d: x - y >= -1e31
Bounds
 x <= 1e30
 -1e35 <= y <= 5
End
