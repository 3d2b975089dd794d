background("skyblue");
sphere(1);
