M = [4-6i 4-6i;4-6i -4+6i];
cB = inv(M)*[52;3^2-5^2+4i*heronf(3,5,sqrt(52))]
