# Install/uninstall the USER-AGGJKR package in a LAMMPS src/ tree
# (legacy make build: 'make yes-user-aggjkr' / 'make no-user-aggjkr').
# mode = 0/1/2 for uninstall/install/update

mode=$1
LC_ALL=C
export LC_ALL

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    cp $1 ..
    if (test $mode = 2) then
      echo "  updating src/$1"
    fi
  fi
}

for file in *.cpp *.h; do
  test -f ${file} && action $file
done
