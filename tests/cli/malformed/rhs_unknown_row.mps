* expect-error: rhs_unknown_row\.mps:13:
* malformed: RHS names an unknown row
NAME          RHS_UNKN
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X1        LIM2               1.0
    X2        COST               2.0   LIM1               1.0
RHS
    RHS       LIM7               4.0
ENDATA
