// finish-nesting: materials nested three deep: an inner material's terms win term by term,
// a colour() inside a material() keeps the outer finish; the exporter writes the merged
// texture on every primitive.
camera(eye = [4, -9, 5], center = [0, 0, 0.5], fov = 35);
light(position = [4, -7, 10]);
background([0.2, 0.2, 0.25]);
material(specular = 0.6, roughness = 0.02, diffuse = 0.7) {
    material(color = [0.8, 0.4, 0.2]) {
        sphere(0.9);
        translate([2, 0, 0]) material(phong = 0.8, diffuse = 0.4) cube(1.4, center = true);
    }
    translate([-2, 0, 0]) color("steelblue") cylinder(h = 1.5, r = 0.7, center = true);
}
