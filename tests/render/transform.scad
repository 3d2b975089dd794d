// transform: non-uniform scale (an ellipsoid from a sphere), mirror, a sheared multmatrix
// on a cube, and a rotated cylinder, in one union with per-part colours.
camera(eye = [7, -9, 6], center = [0, 0, 0.5], up = [0, 0, 1], fov = 36);
light(position = [-4, -10, 12]);
background([0.6, 0.65, 0.7]);
union() {
    translate([-2, 0, 0.5]) scale([1.5, 0.8, 0.6]) material(color = [0.8, 0.3, 0.3]) sphere(1);
    mirror([1, 0, 0]) translate([-2, 1.5, 0]) material(color = [0.3, 0.3, 0.8]) cube([1, 1, 2]);
    multmatrix([[1, 0.4, 0, 0.5], [0, 1, 0.3, -1.5], [0, 0, 1, 0], [0, 0, 0, 1]])
        material(color = [0.3, 0.8, 0.3], phong = 0.5) cube([1.2, 1.2, 1.2]);
    translate([0, 1.5, 1]) rotate([30, 60, 10]) material(color = [0.9, 0.8, 0.2])
        cylinder(h = 2, r = 0.5, center = true);
}
