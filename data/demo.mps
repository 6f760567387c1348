* discern demo LP: a small production plan, written by hand (fixed-column MPS,
* which free-format readers read as well).
*
*   maximize  3 x1 + 2 x2 + 4 x3 - x4
*   subject to
*     CAP:    x1 +  x2 + 2 x3        <= 10
*     MIX:  2 x1        +   x3 + x4  >=  4
*     BAL:    x1 -  x2 +   x3 - x4   =   1
*     RNG:           x2 +   x3       in [2, 6]   (G row with RANGES entry 4)
*     0 <= x1 <= 4,  x2 >= 0,  0 <= x3 <= 3,  x4 free
*
* Optimum (unique): x1 = 4, x2 = 6, x3 = 0, x4 = -3, objective 27.
* (Eliminating x4 = x1 - x2 + x3 - 1 leaves max 2 x1 + 3 x2 + 3 x3 + 1 with
*  x2 + 2 x3 <= 10 - x1 and x2 + x3 <= 6; x1 = 4 and x2 + 2 x3 <= 6 force x3 = 0.)
NAME          DEMO
OBJSENSE
    MAX
ROWS
 N  PROFIT
 L  CAP
 G  MIX
 E  BAL
 G  RNG
COLUMNS
    X1        PROFIT             3.0   CAP                1.0
    X1        MIX                2.0   BAL                1.0
    X2        PROFIT             2.0   CAP                1.0
    X2        BAL               -1.0   RNG                1.0
    X3        PROFIT             4.0   CAP                2.0
    X3        MIX                1.0   BAL                1.0
    X3        RNG                1.0
    X4        PROFIT            -1.0   MIX                1.0
    X4        BAL               -1.0
RHS
    RHS       CAP               10.0   MIX                4.0
    RHS       BAL                1.0   RNG                2.0
RANGES
    RNG       RNG                4.0
BOUNDS
 UP BND       X1                 4.0
 UP BND       X3                 3.0
 FR BND       X4
ENDATA
