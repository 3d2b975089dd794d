// A scope's assignments all run first, in order, before its module calls and echoes.
echo(area);          // prints 50, though `area` is assigned below
width = 10;
area = width * 5;
