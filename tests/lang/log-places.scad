// log-places.scad - where OpenSCAD's log puts a message's place: nowhere for a missing
// include or library; after the tab-indented lines that belong to the message.
include <nosuch.scad>
use <nolib.scad>
echo([1, "a"] < [1, 2]);
echo(1);
