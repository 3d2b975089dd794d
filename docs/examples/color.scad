color("red") cube(1);
color("SteelBlue", alpha = 0.5) cube(1);  // CSS names, any case
color("#f80") cube(1);                    // #rgb, #rgba, #rrggbb, #rrggbbaa
color([0.2, 0.8, 0.2, 1]) cube(1);        // [r, g, b] or [r, g, b, a], 0 to 1
