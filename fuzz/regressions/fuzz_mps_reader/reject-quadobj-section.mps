NAME QUAD
ROWS
 N obj
 L c
COLUMNS
 x obj 1 c 1
 y obj 1 c 1
RHS
 RHS c 4
QUADOBJ
 x x 2
 x y 1
QCMATRIX c
 y y 1
ENDATA
