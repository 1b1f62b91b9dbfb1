/* test_random_known.h - cases of the default seed that fail for a reported
 * bug (letters in test_random.c), as {index, letter}.  None at present. */
