// helper of include-chain.scad
depth = ;
