<skeleton name="café" version="1">
</skeleton>
