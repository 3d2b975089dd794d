ellipsoid([3, 2, 1]);                          // semi-axes along X, Y, Z
translate([8, 0, 0]) ellipsoid(1.5);           // one number: a sphere of radius 1.5
