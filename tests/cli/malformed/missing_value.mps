* expect-error: missing_value\.mps:10:
* malformed: a COLUMNS entry without a value
NAME          MISSING_
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X2        COST
RHS
    RHS       LIM1               4.0   LIM2               1.0
ENDATA
