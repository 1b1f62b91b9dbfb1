/* check_fixture.c - a unit "binary" of the runner's self-test built on the
 * real tests/unit/check.h: three checks pass and two fail, so its RESULT
 * line must read "RESULT 3 2 check" and its status be 1. */
#include "check.h"

int main(void)
{
	CHECK(2 + 2 == 4, "2 + 2 is 4");
	/* 0.1 + 0.2 is 0.30000000000000004 in binary64: 5.6e-17 off, inside 1e-15 */
	CHECK_NEAR(0.1 + 0.2, 0.3, 1e-15, 0, "0.1 + 0.2");
	CHECK_STR("el18", "el18", "a name");
	/* 1.0 against 1.1: 0.1 off, outside 0.05 */
	CHECK_NEAR(1.0, 1.1, 0.05, 0, "one against 1.1");
	CHECK_STR("el18", "db_642", "another name");
	return check_done("check");
}
