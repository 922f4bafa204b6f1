// fsirun: placeholder entry point until the driver lands (issue 5).
int main() { return 0; }
