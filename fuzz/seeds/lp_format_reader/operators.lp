\ Every comparison spelling, signs, constants on the left, an indicator, a row over two lines.
Maximize
 profit: 2x + 3.5 y - .5e1 z + - w + 1.5
Subject To
 c1: x + y <= 4
 c2: x - 2 y =< 6
 c3: - - x + 3 >= -2
 c4: x + y => 1
 c5: 2 x + 2 x = 6
 c6: x - y < 7
 c7: y + z > -1
 c8: x + y + z
     + w <= +inf
 i1: b = 1 -> x + y <= 3
 i2: b = 0 -> z >= 1
Bounds
 0 <= x <= 3
 y >= -1
 z free
 -inf <= w <= 8
 10 >= v
 u = 2.5
Binary
 b
End
