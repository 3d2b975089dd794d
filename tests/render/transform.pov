// transform: the POV-Ray twin of transform.scad, written by hand; mirror is scale -x.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <7, -9, 6>;
#declare T = <0, 0, 0.5>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(36 / 2)) up U
         right R * image_width / image_height }
light_source { <-4, -10, 12> color rgb <1, 1, 1> }
background { rgb <0.6, 0.65, 0.7> }
union {
    sphere { 0, 1 pigment { rgb <0.8, 0.3, 0.3> } scale <1.5, 0.8, 0.6> translate <-2, 0, 0.5> }
    box { <0, 0, 0>, <1, 1, 2> pigment { rgb <0.3, 0.3, 0.8> } translate <-2, 1.5, 0> scale <-1, 1, 1> }
    box { <0, 0, 0>, <1.2, 1.2, 1.2> pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.5 }
          matrix <1, 0, 0,  0.4, 1, 0,  0, 0.3, 1,  0.5, -1.5, 0> }
    cylinder { <0, 0, -1>, <0, 0, 1>, 0.5 pigment { rgb <0.9, 0.8, 0.2> }
               rotate <30, 60, 10> translate <0, 1.5, 1> }
}
