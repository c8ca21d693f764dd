// fibregen test: a 2 x 1 rectangle with named groups, meshed into quads by fibregen
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 2, 1};
Physical Surface("membrane") = {1};
Physical Curve("rim") = {1, 2, 3, 4};
