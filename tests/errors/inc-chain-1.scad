// helper of include-chain.scad
include <inc-chain-2.scad>
