# Install/unInstall package files in LAMMPS (legacy make build, see doc/Install.rst)
# mode = 0/1/2 for uninstall/install/update
#
#   ln -s /path/to/sphdem/src/SPHDEM lammps/src/SPHDEM     (or cp -r)
#   cd lammps/src && make yes-sph yes-sphdem && make mpi
#
# Copies the SPHDEM style sources into lammps/src (not sphdem_plugin.cpp, the plugin entry
# point) and adds -I../SPHDEM to PKG_INC in Makefile.package for the header-only physics/.

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

# The LAMMPS src directory. LAMMPS's own Install.sh files write to "..", which for a
# symlinked src/SPHDEM is the parent of the link's target (our repository), not lammps/src.
# make runs us after "cd SPHDEM", so the logical working directory names the link.

lmpsrc=${PWD%/*}
if (test -z "$PWD") || (test ! -f "$lmpsrc/Makefile.package.empty") || (test ! -f "$lmpsrc/Depend.sh"); then
  echo "SPHDEM Install.sh: run it through 'make yes-sphdem' / 'make no-sphdem' in lammps/src"
  echo "  (cannot find the LAMMPS src directory from PWD=$PWD)"
  exit 1
fi

# SPHDEM needs atom_style sph of the SPH package

if (test $mode = 1) then
  if (test ! -e "$lmpsrc/atom_vec_sph.cpp") then
    echo "Must install SPH package with SPHDEM (make yes-sph)"
    exit 1
  fi
fi

# arg1 = file, arg2 = file it depends on

action () {
  if (test $mode = 0) then
    rm -f "$lmpsrc/$1"
  elif (! cmp -s $1 "$lmpsrc/$1") then
    if (test -z "$2" || test -e "$lmpsrc/$2") then
      cp $1 "$lmpsrc/"
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e "$lmpsrc/$2") then
      rm -f "$lmpsrc/$1"
    fi
  fi
}

# all package files, except the plugin entry point

for file in *.cpp *.h; do
  test "${file}" = "sphdem_plugin.cpp" && continue
  case "${file}" in
    # /omp variants only with the OPENMP package installed (make yes-openmp)
    *_omp.cpp|*_omp.h) test -f ${file} && action $file thr_omp.h ;;
    *) test -f ${file} && action $file ;;
  esac
done

# edit Makefile.package: the header-only physics/ stays in src/SPHDEM/physics; compiles run
# in src/Obj_<machine>, so the path is ../SPHDEM

if (test $mode = 1) then

  if (test -e "$lmpsrc/Makefile.package") then
    sed -i -e 's|-I\.\./SPHDEM ||g' "$lmpsrc/Makefile.package"
    sed -i -e 's|^PKG_INC =[ \t]*|&-I../SPHDEM |' "$lmpsrc/Makefile.package"
  fi

elif (test $mode = 0) then

  if (test -e "$lmpsrc/Makefile.package") then
    sed -i -e 's|-I\.\./SPHDEM ||g' "$lmpsrc/Makefile.package"
  fi

fi
