* expect-error: bad_bound_order\.mps:16:
* malformed: lower bound 5 above upper bound 4
NAME          BAD_BOUN
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X1        LIM2               1.0
    X2        COST               2.0   LIM1               1.0
RHS
    RHS       LIM1               4.0   LIM2               1.0
BOUNDS
 LO BND       X1                 5.0
 UP BND       X1                 4.0
ENDATA
