\ Numbers that are not numbers as a whole, names that break the rules (all rejected).
Minimize
 obj: 3.0.1 x + 1e400 y + 1.5.z + .w + 2c + größe
Subject To
 2: x >= 1
 inf: y >= 1
 c: x <= 1e-400
Lazy Constraints
 l: x + y >= 1
Semi-Continuous
 x
End
