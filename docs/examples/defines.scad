// Try: qcsg check -D 'n=5' -D 'label="big"' defines.scad
n = 3;
label = "small";
for (i = [1 : n]) translate([i * 2, 0, 0]) cube(1);
echo(n = n, label = label);
