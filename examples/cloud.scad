// cloud.scad - 10,000 spheres scattered by seeded random numbers into a ball-shaped cloud.
// rands(min, max, count, seed) gives the same numbers on every run (and the same as
// OpenSCAD for that seed), so the picture is reproducible; change `seed` for another cloud.
//
//   qcsg render examples/cloud.scad -o cloud.png -W 640 -H 480
//   qcsg render examples/cloud.scad -D seed=7 -D count=2000 -o cloud2.png

count  = 10000;     // number of spheres
seed   = 42;        // the random seed
radius = 50;        // radius of the cloud

// Four random numbers per sphere: a direction (two angles), a distance and a size.
u = rands(0, 1, 4 * count, seed);

// Uniform in the ball: the azimuth phi, cos(theta) uniform in [-1, 1], and the cube root of a
// uniform number for the distance, so the outer shells (bigger) get more spheres.
function point(i) =
    let (phi = 360 * u[4 * i], ct = 2 * u[4 * i + 1] - 1, st = sqrt(1 - ct * ct),
         d = radius * pow(u[4 * i + 2], 1 / 3))
    d * [st * cos(phi), st * sin(phi), ct];

// Three colours, one third of the spheres each (by index, so it is random in space).
palette = [[0.9, 0.35, 0.1], [0.95, 0.75, 0.15], [0.2, 0.45, 0.85]];
for (c = [0 : 2])
    material(color = palette[c], phong = 0.6, phong_size = 50)
        for (i = [c : 3 : count - 1])
            translate(point(i)) sphere(0.6 + 1.2 * u[4 * i + 3]);

camera(eye = [150, -190, 120], center = [0, 0, 0], fov = 25);
light(position = [200, -120, 250]);
light(position = [-200, -150, 50], color = [0.3, 0.3, 0.35], shadowless = true);
background([0.05, 0.06, 0.1]);
