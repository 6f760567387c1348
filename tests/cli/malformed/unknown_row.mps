* expect-error: unknown_row\.mps:10:
* malformed: COLUMNS names a row that ROWS does not declare
NAME          UNKNOWN_
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X1        NOPE               1.0
RHS
    RHS       LIM1               4.0   LIM2               1.0
ENDATA
