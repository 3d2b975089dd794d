// 10^8 cubes: the scene limit stops the run.
// args: --max-nodes 1000
// expect-error: 5:39: the scene has more than 1000 solids (raise the limit with --max-nodes)
// expect-exit: 65
for (i = [0:9998]) for (j = [0:9998]) cube(1);
