* a NAME card in Latin-1 (the byte 0xE9): --json still prints the answer
NAME          CAFÉ
ROWS
 N  obj
 L  cap
COLUMNS
    x         obj       -1.0       cap        1.0
RHS
    rhs       cap        4.0
BOUNDS
 UP bnd       x          3.0
ENDATA
