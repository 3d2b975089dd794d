include <lib/parts.scad>     // the whole file, as if pasted here
bolt_len = 20;               // overrides the library default, everywhere
echo(mass = bolt_mass());    // 10
