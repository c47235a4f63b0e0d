# Sourced by the Jena drivers' scripts: sets $cp, the class path of Debian's Jena 4.5.0 with an
# overlay jar that lets it start (its relocated xerces classes look for their message bundles
# under xerces/impl/...), in $work (created).
mkdir -p "$work/classes" "$work/overlay"
if [ ! -f "$work/xerces-overlay.jar" ]; then
  (cd "$work/overlay" &&
   unzip -qo /usr/share/java/jena-core.jar 'org/apache/jena/ext/xerces/impl/msg/*' \
     'org/apache/jena/ext/xerces/impl/xpath/regex/*' &&
   mkdir -p xerces/impl/xpath &&
   cp -r org/apache/jena/ext/xerces/impl/msg xerces/impl/ &&
   cp -r org/apache/jena/ext/xerces/impl/xpath/regex xerces/impl/xpath/ &&
   jar cf "$work/xerces-overlay.jar" xerces)
fi
cp="/usr/share/java/*:$work/xerces-overlay.jar:$work/classes"
