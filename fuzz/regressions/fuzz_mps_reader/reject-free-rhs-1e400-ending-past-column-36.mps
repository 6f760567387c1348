NAME t
ROWS
 N obj
 L c
COLUMNS
    x         obj       1            c         1
RHS
    RHS       c                 1e400
ENDATA
