width = 10;
echo(area = width * heigth);     // a typo: heigth is unknown
cube(width);
