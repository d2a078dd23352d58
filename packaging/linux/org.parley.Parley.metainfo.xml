<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.parley.Parley</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Parley</name>
  <summary>Turn speech into animated 3D face meshes</summary>
  <description>
    <p>Parley animates a face mesh from speech. Its network follows Wu et al. (ACM MM 2023):
    speech features are modulated by the talking style of any reference clip, decoded without
    autoregression, and turned into vertex motion through one sparse embedding whose elements each
    drive one facial region.</p>
    <p>Mix talking styles by dragging reference clips onto a mixer, scale the motion of single
    facial regions, train on your own 4D captures or on the built-in synthetic corpus, and export
    OBJ sequences, PC2 and MDD point caches for Blender and other tools.</p>
  </description>
  <launchable type="desktop-id">org.parley.Parley.desktop</launchable>
  <provides><binary>parley</binary><binary>parley-cli</binary></provides>
  <categories><category>Graphics</category><category>3DGraphics</category></categories>
  <releases><release version="0.1.0" date="2026-12-12"/></releases>
  <content_rating type="oars-1.1"/>
</component>
