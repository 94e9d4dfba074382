a = 2
qinv(Q)
help sumsq
a*3
