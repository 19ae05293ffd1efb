#include "app/commands.h"

int main(int argc, char** argv) { return unthrottled::run_cli(argc, argv); }
