// module without a name.
// expect-error: 4:8: expected a module name after 'module', found '('
// expect-exit: 65
module () {}
