NAME FREEBAD
ROWS
 N obj
 L c
 G d
COLUMNS
 x obj 1 c 1e400
 y obj 3.0.1 d 1
 z obj 1e-400 c +-1
 w obj 0x10 d 1.5e
RHS
 RHS c 1e308 d -1e309
BOUNDS
 UP BND x 1.0.0
 LO BND y 1e+400
ENDATA
