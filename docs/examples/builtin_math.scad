echo(sin(30), cos(60), tan(45), sin(180), cos(90), tan(90));     // degrees, exact at 30/45/90
echo(asin(0.5), acos(0.5), atan(1), atan2(1, -1));
echo(abs(-3), sign(-2), floor(-1.5), ceil(-1.5), round(2.5), round(-2.5));
echo(pow(2, 10), sqrt(2), exp(1), ln(10), log(1000), log(2, 8));
echo(min(3, 1, 2), max([4, 9, 2]), sqrt(-1), ln(0));
echo(rands(0, 1, 2, 42));                                       // seeded: reproducible
