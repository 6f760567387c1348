* Free-MPS twin of fixed_spaces.mps: the same model, blanks in names written as '_', set names
* written out, fields at no particular columns.
NAME FIXED
ROWS
 N COST
 L LIM_1
 G LIM_2
 E BAL
COLUMNS
 X_ONE COST 1. LIM_1 1.
 X_ONE BAL 1.
 Y_TWO COST 2. LIM_2 1.
 Y_TWO BAL -1.
RHS
 RHS LIM_1 4. LIM_2 1.
 RHS COST -3.
RANGES
 RNG_1 BAL 2.
BOUNDS
 UP BND_1 X_ONE 3.
 MI BND_1 Y_TWO
ENDATA
