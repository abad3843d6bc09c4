// Sphere (radius 0.5) in a cube [-2, 2]^3: unstructured tetrahedra
SetFactory("OpenCASCADE");
Mesh.MshFileVersion = 2.2;

Box(1) = {-2, -2, -2, 4, 4, 4};
Sphere(2) = {0, 0, 0, 0.5};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };

sphere() = Surface In BoundingBox{-0.6, -0.6, -0.6, 0.6, 0.6, 0.6};
all() = Surface{:};
farField() = all();
farField() -= sphere();

Physical Surface("sphere") = sphere();
Physical Surface("farField") = farField();
Physical Volume("fluid") = {3};

// Fine on the sphere, coarse outside
Mesh.MeshSizeMin = 0.08;
Mesh.MeshSizeMax = 0.6;
Field[1] = Distance;
Field[1].SurfacesList = {sphere()};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.1;
Field[2].SizeMax = 0.6;
Field[2].DistMin = 0.0;
Field[2].DistMax = 1.5;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
