Minimize
 obj: x^2
End
