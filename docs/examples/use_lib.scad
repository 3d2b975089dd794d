use <lib/parts.scad>         // modules and functions only
bolt(len = 6);
echo(mass = bolt_mass());    // 5: the library's own bolt_len
