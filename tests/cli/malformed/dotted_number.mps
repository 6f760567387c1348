* expect-error: dotted_number\.mps:13: field 'value': bad number '3\.0\.1'
* malformed: an RHS value that is a number only up to its second period
NAME          DOTTED
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X1        LIM2               1.0
    X2        COST               2.0   LIM1               1.0
RHS
    RHS       LIM1               3.0.1
ENDATA
