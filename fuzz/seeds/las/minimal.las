~C
 DEPT.F :
 INC.DEG :
 AZI.DEG :
~A
0 0 0
