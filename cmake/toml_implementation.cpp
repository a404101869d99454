// toml++'s implementation, compiled once into leeway_io (Debian ships toml++ as a shared
// library; compiling it in means programs linking the installed Leeway need no toml++ of their
// own). Every other file sees toml++ with TOML_HEADER_ONLY=0 through the leeway_toml target.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
