// mesh: the POV-Ray twin of mesh.scad, written by hand: mesh2 with inside_vector for the
// closed meshes, so CSG can tell their inside.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <4, -5, 3.5>;
#declare T = <0, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(35 / 2)) up U
         right R * image_width / image_height }
light_source { <6, -3, 8> color rgb <1, 1, 1> }
background { rgb <0.15, 0.15, 0.2> }
difference {
    mesh2 {
        vertex_vectors { 6, <1, 0, 0>, <-1, 0, 0>, <0, 1, 0>, <0, -1, 0>, <0, 0, 1>, <0, 0, -1> }
        face_indices { 8, <0, 2, 4>, <0, 5, 2>, <0, 4, 3>, <0, 3, 5>,
                          <1, 4, 2>, <1, 2, 5>, <1, 3, 4>, <1, 5, 3> }
        inside_vector <0, 0, 1>
        translate <-1.2, 0, 0>
    }
    sphere { <-1.2, -0.6, 0.6>, 0.6 }
    pigment { rgb <0.9, 0.6, 0.2> }
}
union {
    mesh2 {
        vertex_vectors { 5, <0.5, -0.75, -0.75>, <2, -0.75, -0.75>, <2, 0.75, -0.75>,
                            <0.5, 0.75, -0.75>, <1.25, 0, 0.75> }
        face_indices { 6, <0, 2, 1>, <0, 3, 2>, <4, 0, 1>, <4, 1, 2>, <4, 2, 3>, <4, 3, 0> }
        inside_vector <0, 0, 1>
    }
    cylinder { <1.25, 0, -1>, <1.25, 0, -0.5>, 0.5 }
    pigment { rgb <0.3, 0.7, 0.9> }
}
