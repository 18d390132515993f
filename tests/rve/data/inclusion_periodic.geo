// Square unit cell [0,1]^2 with a centred circular inclusion (physical 1: matrix, 2: inclusion),
// periodic opposite edges, all-quad mesh. gmsh -2 -format msh2 inclusion_periodic.geo
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Disk(2) = {0.5, 0.5, 0, 0.25};
BooleanFragments{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Mesh.CharacteristicLengthMax = 0.08;
Periodic Curve{3} = {2} Translate{1, 0, 0};
Periodic Curve{4} = {1} Translate{0, 1, 0};
Physical Surface(1) = {3};
Physical Surface(2) = {2};
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;
Mesh.Algorithm = 6;
