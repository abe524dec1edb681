// rasterkit — the command line.
//   rasterkit render   [--scene NAME | --model FILE] [camera] --out FILE...   a frame or a sequence
//   rasterkit scenes                                                          the built-in scenes
//   rasterkit figures  --out DIR                                              every figure of the guide
//   rasterkit info     FILE                                                   what a model holds
//   rasterkit matrices --scene NAME [--camera NAME]                           a scene's matrices
//   rasterkit compare  A B                                                    mean difference and SSIM
// Exit status: 0 success, 1 input/output error, 2 usage error (tools/cli_errors.h), 128 + N when
// stopped by signal N (SIGINT, SIGTERM, SIGHUP) — without leaving a partial or temporary file.
// Errors are one line on stderr; success prints nothing but what a command is asked to show.
#include "tools/rasterkit_main.h"

int main(int argc, char** argv) { return rk::cli::rasterkit_main(argc, argv); }
