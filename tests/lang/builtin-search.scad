// builtin-search.scad - every form of search(): a number, a string in a string, a string in
// a table (first characters of a column, with the invalid-entry and not-found warnings),
// vectors of terms, num_returns (0 = all, 1 = flat, n, and odd values) and index_col.
echo(search("b","abcb"), search("b","abcb",0), search("b","abcb",1), search("b","abcb",2), search("x","abc"), search("x","abc",0));
echo(search("ab","abcab"), search("ab","abcab",0), search("ab", "abcab", 2), search("", "abc"), search("a", ""), search("é", "aébé", 0));
echo(search(1, [1,2,1]), search(1, [1,2,1], 0), search(5, [1,2]), search([1,2], [1,2,1]), search([1,2], [1,2,1], 0), search([1,5], [1,2,1]), search([1,5], [1,2,1], 0));
echo(search(3, [[1,2],[3,4],[3,5]]), search(3, [[1,2],[3,4],[3,5]], 0), search(4, [[1,2],[3,4]], 1, 1), search(4, [[1,2],[3,4]], 0, 1));
echo(search("a", [["a",1],["b",2],["a",3]]), search("a", [["a",1],["b",2],["a",3]], 0), search(["a","b"], [["a",1],["b",2],["a",3]], 0));
echo(search([[1,2]], [[1,2],[3,4]]), search([[3,4]], [[1,2],[3,4]]), search([[1,2]], [[1,2],[3,4]], 0));
echo(search("abc", ["a", "b", "c", "a"]), search("a", ["abc", "a"]), search(["abc"], ["abc", "a"]), search("abc", [["abc", 1]]));
echo(search(), search(1), search(1, 2), search(1, [1], "a"), search(1, [1], 1, "a"), search(undef, [undef, 1]), search(true, [1, true]), search(1, "a1"));
echo(search(1, [1,2], -1), search(1, [1,1], 1.7), search(1, [[1],[1,2]], 1, 5), search("a", "aaa", 2), search(["a"], "aaa", 2), search([], [1,2]), search("a", [1:3]));
echo(search([1:3], [1,2,3]), search(2, [1:3]), search("lo", "hello world", 0), search([undef], [undef]), search([[]], [[]]));
echo(search("abc", "xyz"), search("ab", "b"), search(["x"], ["x"]), search("a", ["a", ["a"]], 0), search(1, [1, [1]], 0));
echo(search("a", "abc", 1, 1), search(1, [[0,1],[1,0]], 0, 1), search([1], [[0,1],[1,0]], 0, 1), search(1, [[0,1],[1,0]], 0, -1));
echo(search(1,[1,1],-1), search("a","aa",-1), search([1],[1,1],-1), search(1, [1,1,1], 2), search([1], [1,1,1], 2));
echo(search(["a"], ["b"]), search([1], "aaa"), search(["a"], "aaa"), search(["a"], "aaa", 0), search([5], [1]), search(["x"], ["y"], 0), search([5], [1], 2));
echo(search(["a"], "aaa", 1), search([1], "a", 2), search([[1]], "a", 2), search(["a", "b"], "ab", 3));
echo(search("a", [["a"]], 1, 1), search("a", [["b","a"]], 1, 1), search("a", [["b","a"]], 1, 2), search("ab", [[1, "b"]], 1, 1));
echo(search("a", [[1, 2]]), search("1", [[1, 2]]), search("a", [["abc"]], 0), search(["a"], [["abc"]], 0));
echo(search(1, [1,2], 0.5), search(1, [1,1], 0.5), search(1,[[1,2]],1,0.9), search(1, [1], 1/0), search(1,[1,1],0/0));
echo(search(3, [1, 3], 1, 0), search([3], [1, [3]], 0), search([[3]], [1, [3]], 0), search([[3]], [[3, 1]], 0));
echo(search(1, [1], 1, 0, 5), search("u", [[undef]]), search("t", [[true]]), search("1", [[12]]));
