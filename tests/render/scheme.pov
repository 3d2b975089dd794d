// scheme: the POV-Ray twin of scheme.scad, written by hand: the scheme colours as srgb.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <12, -15, 10>;
#declare T = <0, 0, 0>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians(30 / 2)) up U
         right R * image_width / image_height }
light_source { <10, -20, 30> color rgb <1, 1, 1> }
background { srgb <255, 255, 229> / 255 }
difference {
    box { <-4, -4, -4>, <4, 4, 4> pigment { srgb <249, 215, 44> / 255 } }
    sphere { 0, 4 pigment { srgb <157, 203, 81> / 255 } translate <2, -2, 2> }
}
