echo(len([1, 2, 3]), len("héllo"), norm([3, 4]), cross([1, 0, 0], [0, 1, 0]));
echo(concat([1, 2], [3], 4, "five"));
table = [[0, 0], [10, 100], [20, 400]];
echo(lookup(5, table), lookup(-1, table), lookup(99, table));   // clamped at the ends
echo(search(3, [1, 3, 5, 3]), search(3, [1, 3, 5, 3], 0));      // first match, all matches
echo(search("b", "abcb"), search("b", "abcb", 0));
pets = [["cat", 4], ["bird", 2], ["dog", 4]];
echo(search(["dog"], pets), search(4, pets, 0, 1));             // match column 0, column 1
