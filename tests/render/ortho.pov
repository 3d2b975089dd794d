// ortho: the POV-Ray twin of ortho.scad, written by hand.  Given up and right, POV-Ray's
// orthographic camera uses them as they are.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <6, -7, 5>;
#declare T = <0, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { orthographic location E direction F up U * 3.5
         right R * 3.5 * image_width / image_height }
light_source { <5, -8, 9> color rgb <1, 1, 1> }
background { rgb <0.9, 0.9, 0.85> }
intersection {
    cylinder { <0, 0, -2>, <0, 0, 2>, 1 }
    cylinder { <0, 0, -2>, <0, 0, 2>, 1 rotate <90, 0, 0> }
    cylinder { <0, 0, -2>, <0, 0, 2>, 1 rotate <0, 90, 0> }
    pigment { rgb <0.4, 0.5, 0.9> } finish { phong 0.4 }
}
