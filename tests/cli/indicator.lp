\ Two indicator constraints; by hand: z = 1 gives x + y <= 3, at best 3 * 3 + 1 = 10; z = 0
\ gives x <= 2, so x = 2, y = 6 and 3 * 2 + 2 * 6 = 18, the optimum, with "off" active.
Maximize
 obj: 3 x + 2 y + z
Subject To
 cap: x + y <= 8
 on: z = 1 -> x + y <= 3
 off: z = 0 -> x <= 2
Bounds
 x <= 6
 y <= 6
Binary
 z
End
