// Placeholder entry point; the driver is source/core/driver.cc.
int main() { return 0; }
