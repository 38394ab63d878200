"""The bus: the Zenoh session, key expressions and message schemas. The only package that imports zenoh."""
