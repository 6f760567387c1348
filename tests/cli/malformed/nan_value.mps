* expect-error: nan_value\.mps:9:
* malformed: a NaN coefficient
NAME          NAN_VALU
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               NaN
    X2        COST               2.0   LIM1               1.0
RHS
    RHS       LIM1               4.0   LIM2               1.0
ENDATA
