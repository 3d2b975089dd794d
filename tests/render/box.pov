// box: the POV-Ray twin of box.scad, written by hand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <7, -8, 6>;
#declare T = <0, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(30 / 2)) up U
         right R * image_width / image_height }
light_source { <10, -4, 12> color rgb <1, 1, 1> }
background { rgb <0.2, 0.2, 0.25> }
box { <-1.5, -1, -0.75>, <1.5, 1, 0.75>
      pigment { rgb <0.8, 0.6, 0.2> } finish { phong 0.6 phong_size 30 }
      rotate <10, 20, 30> }
