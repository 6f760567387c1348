\ data/demo.mps in CPLEX LP format: optimum x1 = 4, x2 = 6, x3 = 0, x4 = -3, objective 27.
Maximize
 profit: 3 x1 + 2 x2 + 4 x3 - x4
Subject To
 cap: x1 + x2 + 2 x3 <= 10
 mix: 2 x1 + x3 + x4 >= 4
 bal: x1 - x2 + x3 - x4 = 1
 rng_lo: x2 + x3 >= 2
 rng_up: x2 + x3 <= 6
Bounds
 0 <= x1 <= 4
 0 <= x3 <= 3
 x4 free
End
