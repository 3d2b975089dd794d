// '$' starts a special variable's name.
// expect-error: 4:5: '$' must be followed by a name
// expect-exit: 65
x = $;
