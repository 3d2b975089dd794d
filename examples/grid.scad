// grid.scad - 1,000 CSG cells in a 10 x 10 x 10 grid, each a little bead: a sphere
// intersected with a cylinder, with a smaller cylinder drilled through it.  The colour of
// each cell comes from its place in the grid, so the cube shows an RGB colour space.
// The kernel's bounding volume hierarchy finds the few cells each ray can meet.
//
//   qcsg render examples/grid.scad -o grid.png -W 640 -H 480
//   qcsg render examples/grid.scad -D n=5 -o grid5.png

n       = 10;       // cells per side
spacing = 3;        // distance between cell centres

module cell() {
    difference() {
        intersection() {
            sphere(1.2);
            cylinder(h = 2, r = 1, center = true);
        }
        cylinder(h = 3, r = 0.5, center = true);   // longer than the bead: a clean hole
    }
}

for (i = [0 : n - 1], j = [0 : n - 1], k = [0 : n - 1])
    translate([i, j, k] * spacing)
        material(color = [0.1 + 0.8 * i / (n - 1), 0.1 + 0.8 * j / (n - 1),
                          0.1 + 0.8 * k / (n - 1)],
                 phong = 0.5, phong_size = 40)
            cell();

c = (n - 1) * spacing / 2;          // the grid's centre
camera(eye = [c + 2.2 * n * spacing, c - 2.8 * n * spacing, c + 2 * n * spacing],
       center = [c, c, c - 0.5], fov = 24);
light(position = [c + 80, c - 50, c + 100]);
light(position = [c - 80, c - 60, c + 20], color = [0.4, 0.4, 0.45], shadowless = true);
background([0.12, 0.12, 0.15]);
