// Copyright (c) 2026 Sweep_mesher_3 contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// This file is part of Sweep_mesher_3, a package built on CGAL (www.cgal.org) but not part of
// its releases. It follows CGAL's license-check convention (<CGAL/license.h>): every public
// header of the package includes it, so that a user can have the compiler report the license
// of what is used:
//   - CGAL_LICENSE_WARNING defined: a warning saying that this package is used under the GPLv3+;
//   - CGAL_LICENSE_ERROR defined: an error, for builds that must not use GPL code.
// Sweep_mesher_3 is offered under the GPLv3+ only. Unlike CGAL's own packages, there is no
// commercial license for it: defining CGAL_SWEEP_MESHER_3_COMMERCIAL_LICENSE changes nothing
// in its terms, and with CGAL_LICENSE_WARNING or CGAL_LICENSE_ERROR the compiler says so.

#ifndef CGAL_LICENSE_SWEEP_MESHER_3_H
#define CGAL_LICENSE_SWEEP_MESHER_3_H

#include <CGAL/config.h>
#include <CGAL/license.h>

#ifdef CGAL_SWEEP_MESHER_3_COMMERCIAL_LICENSE

#  if defined(CGAL_LICENSE_WARNING)
     CGAL_pragma_warning("CGAL_SWEEP_MESHER_3_COMMERCIAL_LICENSE is defined, but no commercial "
                         "license exists for the package Sweep_mesher_3: "
                         "it is used under the terms of the GPLv3+.")
#  endif // CGAL_LICENSE_WARNING

#  ifdef CGAL_LICENSE_ERROR
#    error "CGAL_SWEEP_MESHER_3_COMMERCIAL_LICENSE is defined, but no commercial license \
exists for the package Sweep_mesher_3: it is used under the terms of the GPLv3+. \
You get this error because CGAL_LICENSE_ERROR is defined."
#  endif // CGAL_LICENSE_ERROR

#else // no CGAL_SWEEP_MESHER_3_COMMERCIAL_LICENSE

#  if defined(CGAL_LICENSE_WARNING)
     CGAL_pragma_warning("The package Sweep_mesher_3 is used under the terms of the GPLv3+.")
#  endif // CGAL_LICENSE_WARNING

#  ifdef CGAL_LICENSE_ERROR
#    error "The package Sweep_mesher_3 is used under the terms of the GPLv3+. \
You get this error because CGAL_LICENSE_ERROR is defined."
#  endif // CGAL_LICENSE_ERROR

#endif // no CGAL_SWEEP_MESHER_3_COMMERCIAL_LICENSE

#endif // CGAL_LICENSE_SWEEP_MESHER_3_H
