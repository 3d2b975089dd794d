echo($fn, $fa, $fs, $t, $preview);
echo($vpr, $vpt, $vpd, $vpf, PI);
sphere(2);                      // $fn, $fa, $fs are recorded, but facet nothing in qcsg
sphere(2, $fn = 8);             // a $-argument applies to this call and what it calls
module detail() echo(fn = $fn);
detail($fn = 100);
