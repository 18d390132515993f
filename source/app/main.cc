// fracas: see include/fracas/core/driver.h.
#include <fracas/core/driver.h>

int main(int argc, char **argv) { return fracas::run_main(argc, argv); }
