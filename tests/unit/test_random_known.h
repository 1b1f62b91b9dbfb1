/* test_random_known.h - cases of the default seed that fail for a reported
 * bug (letters in test_random.c), as {index, letter}: the 34 cases of the
 * 3000-case sweep (TS_RANDOM_CASES=3000) whose braking work under the
 * braking-force model is off (W). */
{73, 'W'}, {268, 'W'}, {392, 'W'}, {500, 'W'}, {574, 'W'}, {678, 'W'},
{722, 'W'}, {823, 'W'}, {846, 'W'}, {914, 'W'}, {1064, 'W'}, {1230, 'W'},
{1277, 'W'}, {1307, 'W'}, {1561, 'W'}, {1611, 'W'}, {1667, 'W'}, {1681, 'W'},
{1807, 'W'}, {1830, 'W'}, {1885, 'W'}, {1931, 'W'}, {1989, 'W'}, {2044, 'W'},
{2046, 'W'}, {2052, 'W'}, {2220, 'W'}, {2228, 'W'}, {2369, 'W'}, {2380, 'W'},
{2522, 'W'}, {2539, 'W'}, {2595, 'W'}, {2852, 'W'},
