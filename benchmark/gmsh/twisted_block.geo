// SPDX-License-Identifier: GPL-3.0-or-later
// Gmsh's version of the built-in case twisted_block: the square [0,1]^2 meshed 10 x 10,
// extruded by 2 along z in 20 layers while turning 90 degrees about its centre line.
n = 10;
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {1, 1, 0};
Point(4) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = n + 1;
Transfinite Surface{1};
Recombine Surface{1};
// Translation {0,0,2}, rotation axis direction {0,0,1} through {0.5,0.5,0}, angle Pi/2.
out[] = Extrude { {0, 0, 2}, {0, 0, 1}, {0.5, 0.5, 0}, Pi/2 } { Surface{1}; Layers{20}; Recombine; };
// Only the hexahedra are saved, as sweep_mesh writes them.
Physical Volume(1) = {out[1]};
