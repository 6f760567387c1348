* An infeasible MILP whose LP relaxation is feasible: 2 x + 2 y + 2 z = 3 with x, y, z binary
* (the left side is even). LP relaxation: x = 1, y = 0.5, z = 0.
NAME          PARITY
ROWS
 N  obj
 E  odd
COLUMNS
    MARKER                 'MARKER'                 'INTORG'
    x         obj       1            odd       2
    y         obj       1            odd       2
    z         obj       1            odd       2
    MARKER                 'MARKER'                 'INTEND'
RHS
    RHS       odd       3
BOUNDS
 UP BND       x         1
 UP BND       y         1
 UP BND       z         1
ENDATA
