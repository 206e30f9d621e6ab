// Found only through `-L lib` (ok_library_path): not in the scene's folder.
#declare LibraryValue = 42;
