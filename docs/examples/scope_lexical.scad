// Normal variables are lexical: a module sees the variables where it is written.
// $-variables are dynamic: a module sees the value of its caller.
size = 1;
$detail = "low";
module show() echo(size = size, detail = $detail);
module caller() {
    size = 99;           // invisible to show(): it was defined at the top level
    $detail = "high";    // visible to show(): it is called from here
    show();
}
caller();
show($detail = "as argument");
