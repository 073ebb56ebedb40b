# basis --at by the Cox-de Boor recursion (issue 12): knots far from zero keep their digits
# (1/48, 23/48, 23/48, 1/48; the power form printed -32), and at the right end u = t_n of
# unclamped knots the curve's span [3, 4] is used: the third derivatives there are the
# left-hand ones, -1, 3, -3, 1 (to the right of 4 they are 0, -1, 3, -3).
splinekit basis --knots=1000000,1000001,1000002,1000003,1000004,1000005,1000006,1000007 --degree 3 --at 1000003.5 --exact --format csv
splinekit basis --knots=0,1,2,3,4,5,6,7 --degree 3 --at 4,4.5 --format csv
splinekit basis --knots=0,1,2,3,4,5,6,7 --degree 3 --at 4 --derivative 3 --exact --format csv
