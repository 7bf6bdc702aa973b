<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-veneerprep-project">
    <comment>VeneerPrep project</comment>
    <sub-class-of type="application/json"/>
    <icon name="veneerprep"/>
    <glob pattern="*.vprep"/>
  </mime-type>
</mime-info>
