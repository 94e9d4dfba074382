U = [1 2 3 4];
U(end)
