i = 1;
union() {            // a module call's { } is a new scope
    i = i + 1;       // reads the outer i
    echo(inner = i);     // 2
}
echo(outer = i);         // 1
if (true) { j = 3; echo(j = j); }   // an if body is a scope too
{ k = 4; }                          // a bare { } is NOT a scope
echo(k = k);                        // 4
