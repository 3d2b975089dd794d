// csg: the POV-Ray twin of csg.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <4, -5, 3.5>;
#declare T = <0, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(30 / 2)) up U
         right R * image_width / image_height }
light_source { <6, -3, 8> color rgb <1, 1, 1> }
background { rgb <0.15, 0.15, 0.2> }
difference {
    intersection {
        box { <-1, -1, -1>, <1, 1, 1> }
        sphere { 0, 1.3 }
    }
    cylinder { <0, 0, -1.5>, <0, 0, 1.5>, 0.6 }
    cylinder { <0, 0, -1.5>, <0, 0, 1.5>, 0.6 rotate <90, 0, 0> }
    cylinder { <0, 0, -1.5>, <0, 0, 1.5>, 0.6 pigment { rgb <0.3, 0.8, 0.4> } rotate <0, 90, 0> }
    pigment { rgb <0.9, 0.6, 0.2> }
}
