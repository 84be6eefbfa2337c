// SPDX-License-Identifier: BSD-3-Clause
// The formats library's blocks of work (Blocks.h) run by VTK's SMP tools, so that the
// backend and thread count the program chose for VTK also parse and format the files.
#ifndef SmpBlocks_h
#define SmpBlocks_h

namespace jitter
{
void RunFormatBlocksWithSmpTools();
}

#endif
