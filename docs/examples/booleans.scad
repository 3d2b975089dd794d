union() { cube(2); sphere(1); }
difference() { cube(2, center = true); sphere(1.2); }    // first child minus the rest
intersection() { cube(2, center = true); sphere(1.3); }
render() cube(1);                                         // recorded, no other effect
