// SPDX-License-Identifier: GPL-3.0-or-later
// Gmsh's version of the built-in case extrusion_1m: the square [0,1]^2 meshed 100 x 100 by
// transfinite interpolation, recombined into quads, extruded by 1 along z in 100 layers.
n = 100;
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
out[] = Extrude {0, 0, 1} { Surface{1}; Layers{n}; Recombine; };
// Only the hexahedra are saved, as sweep_mesh writes them.
Physical Volume(1) = {out[1]};
