// mesh-smooth: the POV-Ray twin of mesh-smooth.scad, written by hand: mesh2 with
// normal_vectors (smooth triangles), and the flat mesh2 of the crease-angle copy.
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
#declare V = array[6] { <1, 0, 0>, <-1, 0, 0>, <0, 1, 0>, <0, -1, 0>, <0, 0, 1>, <0, 0, -1> }
mesh2 {
    vertex_vectors { 6, V[0], V[1], V[2], V[3], V[4], V[5] }
    normal_vectors { 6, V[0], V[1], V[2], V[3], V[4], V[5] }
    face_indices { 8, <0, 2, 4>, <0, 5, 2>, <0, 4, 3>, <0, 3, 5>,
                      <1, 4, 2>, <1, 2, 5>, <1, 3, 4>, <1, 5, 3> }
    inside_vector <0, 0, 1>
    pigment { rgb <0.9, 0.6, 0.2> }
    finish { phong 0.6 }
    translate <-1.2, 0, 0>
}
mesh2 {
    vertex_vectors { 6, V[0], V[1], V[2], V[3], V[4], V[5] }
    face_indices { 8, <0, 2, 4>, <0, 5, 2>, <0, 4, 3>, <0, 3, 5>,
                      <1, 4, 2>, <1, 2, 5>, <1, 3, 4>, <1, 5, 3> }
    inside_vector <0, 0, 1>
    pigment { rgb <0.3, 0.7, 0.9> }
    translate <1.2, 0, 0>
}
