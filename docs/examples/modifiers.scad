difference() {
    cube(10, center = true);
    #cylinder(h = 12, r = 2, center = true);   // highlight: used, and marked
}
%sphere(8);                                     // background: kept but marked
*cube(100);                                     // disabled: dropped entirely
