* expect-error: value_past_field\.mps:13:37: field 'fixed columns': '1e400' \(columns 33-37\) runs past field 4 \(columns 25-36\)
* malformed: a fixed-format RHS line (blank set name) whose value runs past column 36
NAME          PASTFLD
ROWS
 N  COST
 L  LIM1
 G  LIM2
COLUMNS
    X1        COST               1.0   LIM1               1.0
    X1        LIM2               1.0
    X2        COST               2.0   LIM1               1.0
RHS
              LIM1              1e400  LIM2      1.0
ENDATA
