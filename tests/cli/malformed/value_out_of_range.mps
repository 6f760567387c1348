* expect-error: value_out_of_range\.mps:13: field 'value': bad number '1e400' \(out of the range of double\)
* malformed: an RHS value beyond the range of double, ending past column 36 (cut there it would be 1e40)
NAME          RANGE
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X1        LIM2               1.0
    X2        COST               2.0   LIM1               1.0
RHS
    RHS       LIM1              1e400
ENDATA
