// inside: the POV-Ray twin of inside.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <0, -6, 1>;
#declare T = <0, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(60 / 2)) up U
         right R * image_width / image_height }
light_source { <2, -3, 4> color rgb <1, 1, 1> }
difference {
    sphere { 0, 8 }
    sphere { 0, 7.5 }
    pigment { rgb <0.8, 0.8, 0.9> }
}
union {
    box { <-1, -1, -1>, <1, 1, 1> }
    cone { <0, 0, 0>, 1.2, <0, 0, 1.5>, 0 translate <0, 0, 1> }
    pigment { rgb <0.9, 0.4, 0.1> } finish { specular 0.3 }
}
