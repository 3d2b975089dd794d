// insolid: the POV-Ray twin of insolid.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <0, -2, 0.5>;
#declare T = <1, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(70 / 2)) up U
         right R * image_width / image_height }
light_source { <0.5, -1, 1> color rgb <1, 1, 1> }
sphere { 0, 1 scale <6, 4, 3> pigment { rgb <0.4, 0.8, 0.6> } finish { phong 0.5 } }
