// import() without a file name.
// expect-error: 4:1: import() needs the name of an .stl or .off file, as file = "name"
// expect-exit: 65
import(convexity = 2);
