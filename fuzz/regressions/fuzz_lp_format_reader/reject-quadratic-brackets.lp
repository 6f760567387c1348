Minimize
 obj: x + [ x ^ 2 ] / 2
End
