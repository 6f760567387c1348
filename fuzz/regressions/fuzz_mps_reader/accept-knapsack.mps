* 0-1 knapsack, 8 items, capacity 17: optimum 31 (items 2, 3, 6, 7), by enumeration of the 256 points
* (LP relaxation 31.25 before cuts: the LP alone does not close it)
NAME          KNAP8
OBJSENSE
    MAX
ROWS
 N  value
 L  cap
COLUMNS
    MARKER                 'MARKER'                 'INTORG'
    x1        value     12           cap       7
    x2        value     11           cap       6
    x3        value     9            cap       5
    x4        value     8            cap       5
    x5        value     7            cap       4
    x6        value     6            cap       3
    x7        value     5            cap       3
    x8        value     3            cap       2
    MARKER                 'MARKER'                 'INTEND'
RHS
    RHS       cap       17
BOUNDS
 UP BND       x1        1
 UP BND       x2        1
 UP BND       x3        1
 UP BND       x4        1
 UP BND       x5        1
 UP BND       x6        1
 UP BND       x7        1
 UP BND       x8        1
ENDATA
