NAME          PASTFLD
ROWS
 N  COST
 L  LIM 1
 G  LIM 2
COLUMNS
    X ONE     COST      1.             LIM 1     1.
    Y TWO     COST      2.             LIM 2     1.
RHS
              LIM 1             1e400
ENDATA
