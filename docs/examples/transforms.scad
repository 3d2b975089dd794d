translate([10, 0, 0]) cube(1);
rotate([90, 0, 0]) cube(1);               // about X, then Y, then Z, in degrees
rotate(a = 45, v = [0, 0, 1]) cube(1);    // about an axis
scale([2, 1, 1]) sphere(1);
mirror([1, 0, 0]) cube(1);                // through the plane x = 0
multmatrix([[1, 0, 0.5, 0], [0, 1, 0, 0], [0, 0, 1, 0]]) cube(1);   // a shear
resize([4, 0, 0], auto = true) sphere(1);
