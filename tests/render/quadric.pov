// quadric: the POV-Ray twin of quadric.scad, written by hand.  Each quadric in an
// intersection is wrapped in a one-child union (reference §13.1-2: POV-Ray's bounds).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <8, -10, 7>;
#declare T = <0, 0, 0.5>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(35 / 2)) up U
         right R * image_width / image_height }
light_source { <6, -9, 14> color rgb <1, 1, 1> }
background { rgb <0.25, 0.2, 0.2> }
intersection {
    union { quadric { <1, 1, -1>, <0, 0, 0>, <0, 0, 0>, -0.5 } }
    box { <-2, -2, -1.5>, <2, 2, 1.5> }
    pigment { rgb <0.3, 0.7, 0.9> }
}
sphere { 0, 1 scale <1.5, 1, 0.7> pigment { rgb <0.9, 0.5, 0.2> } translate <0, 3, 0> }
intersection {
    union { quadric { <1, 1, 0>, <0, 0, 0>, <0, 0, -0.5>, 0 } }
    plane { z, 2 }
    pigment { rgb <0.5, 0.9, 0.4> }
    translate <3, 0, -1>
}
