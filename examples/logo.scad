// logo.scad - the classic CSG logo: a cube intersected with a sphere, minus three cylinders.
// Start here.  The solid below is plain OpenSCAD; qcsg evaluates it to exact solids (no facets)
// and ray-traces it.  The last lines (material, camera, light, background) are qcsg extensions
// that set the look; OpenSCAD ignores them with a warning.
//
//   qcsg render examples/logo.scad -o logo.png -W 640 -H 480
//
// Try: change `size` or `hole`, and render again.

size = 15;          // edge of the cube; the sphere's radius is 2/3 of it
hole = 5;           // radius of the three cylindrical holes

material(color = [0.9, 0.55, 0.05], phong = 0.6, phong_size = 50)
    difference() {
        intersection() {
            cube(size, center = true);
            sphere(size * 2 / 3);
        }
        // One cylinder along each axis; they are longer than the cube, so they cut cleanly.
        for (r = [[0, 0, 0], [90, 0, 0], [0, 90, 0]])
            rotate(r) cylinder(h = 2 * size, r = hole, center = true);
    }

// A soft grey floor just under the part (a half-space: everything below z = -size/2 - 0.5).
material(color = [0.75, 0.75, 0.78], diffuse = 0.7)
    plane(n = [0, 0, 1], d = -size / 2 - 0.5);

camera(eye = [32, -42, 28], center = [0, 0, -1], fov = 30);
light(position = [60, -40, 90]);                                   // key light, casts shadows
light(position = [-50, -30, 20], color = [0.35, 0.35, 0.4], shadowless = true);   // fill
background([0.85, 0.88, 0.95]);

echo("the CSG logo: a cube intersected with a sphere, minus three cylinders");
