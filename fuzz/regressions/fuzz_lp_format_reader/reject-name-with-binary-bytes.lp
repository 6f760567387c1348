Minimize
 obj: x + yÿ[31m
End
