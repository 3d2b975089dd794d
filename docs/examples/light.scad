light(position = [10, -10, 20]);                               // white point light
light(position = [-10, -5, 5], color = [0.3, 0.3, 0.4], shadowless = true);
light(direction = [0, 0, 1], color = "lightyellow");           // sunlight from above (+Z)
light(position = [0, 0, 8], fade_distance = 5, fade_power = 2);
sphere(3);
