* Fixed-column MPS with blanks inside names and blank RHS/BOUNDS set names.
* Columns: 2-3 type, 5-12 name, 15-22 name, 25-36 value, 40-47 name, 50-61 value.
NAME          FIXED SP
ROWS
 N  COST
 L  LIM 1
 G  LIM 2
 E  BAL
COLUMNS
    X ONE     COST                1.   LIM 1               1.
    X ONE     BAL                 1.
    Y TWO     COST                2.   LIM 2               1.
    Y TWO     BAL                -1.
RHS
              LIM 1               4.   LIM 2               1.
              COST               -3.
RANGES
    RNG 1     BAL                 2.
BOUNDS
 UP BND 1     X ONE               3.
 MI           Y TWO
ENDATA
