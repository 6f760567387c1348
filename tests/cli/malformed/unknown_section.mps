* expect-error: unknown_section\.mps:12:
* malformed: a misspelt section header
NAME          UNKNOWN_
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X1        LIM2               1.0
    X2        COST               2.0   LIM1               1.0
RHSS
    RHS       LIM1               4.0
ENDATA
