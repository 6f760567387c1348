\ Names with every symbol the format allows, and a 40-character name.
Minimize
 cost#1: a!b + a"b + a#b + a$b + a%b + a&b + a(b) + a/b + a,b + a.b + a;b + a?b + a@b + a_b
   + a`b + a'b + a{b} + a|b + a~b + _under + x.1.2 + abcdefghijabcdefghijabcdefghijabcdefghij
Subject To
 r(1): a!b + a"b >= 1
 r{2}: a.b - x.1.2 = 0
 r|3: _under + a~b <= 10
Generals
 a#b a$b
SOS
 s.1: S1:: a!b:1 a"b:2
End
