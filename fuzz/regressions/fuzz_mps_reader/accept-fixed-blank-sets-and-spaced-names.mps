* Fixed MPS: names with spaces, blank set names, values that fill their 12 columns.
NAME          SPACED
ROWS
 N  OBJ FN
 L  CAP A
 G  NEED B
 E  FLOW C
 L  SPARE
COLUMNS
    MAKE X    OBJ FN    -1.000000000   CAP A     2.5
    MAKE X    FLOW C    1              NEED B    +1.25E+00
    BUY Y     OBJ FN    3              FLOW C    -1.
    BUY Y     SPARE     .5
    MARKER    'MARKER'                 'INTORG'
    INT Z     OBJ FN    1e-3           CAP A     1
    MARKER    'MARKER'                 'INTEND'
RHS
              CAP A     100.00000000   NEED B    1
              OBJ FN    -12.5
    RHS 2     SPARE     7
RANGES
              FLOW C    -4             CAP A     1e30
BOUNDS
 UP           MAKE X    40
 MI           BUY Y
 UP BND       BUY Y     8.000000E+01
 LI           INT Z     -3
 UI           INT Z     9
 PL BND       MAKE X
ENDATA
